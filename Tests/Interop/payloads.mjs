// The messages the topic peers send and how they report the ones they receive. The image's
// pixels follow a fixed pattern, byte i = top byte of (i × 2654435761 mod 2^32), which the C#
// side computes too; a received image is reported by its length and SHA-256, not its bytes.
import { createHash } from 'node:crypto';

/** The pattern's first `length` bytes. */
export function patternBytes(length) {
  const bytes = new Uint8Array(length);
  for (let i = 0; i < length; i++) {
    bytes[i] = Math.imul(i, 2654435761) >>> 24;
  }

  return bytes;
}

/** A header of the dialect that `type` belongs to: ROS 2 names are `pkg/msg/Name`. */
function header(type, frameId) {
  return type.includes('/msg/')
    ? { stamp: { sec: 1700000000, nanosec: 5 }, frame_id: frameId }
    : { seq: 7, stamp: { secs: 1700000000, nsecs: 5 }, frame_id: frameId };
}

/**
 * A mono8 image of `width` × `height` pattern bytes. `encoding` is how its uint8[] travels:
 * `base64` (as rosbridge sends it) or `array` (a list of numbers, which rosbridge also accepts).
 */
export function image(type, width, height, frameId, encoding) {
  const bytes = patternBytes(width * height);
  return {
    header: header(type, frameId),
    height,
    width,
    encoding: 'mono8',
    is_bigendian: 0,
    step: width,
    data: encoding === 'array' ? Array.from(bytes) : Buffer.from(bytes).toString('base64'),
  };
}

/** What a test needs to know of a received image: its fields, and its data's form, length and hash. */
export function describeImage(message) {
  const { data, ...fields } = message;
  let bytes;
  let form;
  if (typeof data === 'string') {
    form = 'base64';
    bytes = Buffer.from(data, 'base64');
  } else if (Array.isArray(data)) {
    form = 'array';
    bytes = Buffer.from(data);
  } else if (data instanceof Uint8Array) {
    // A CBOR byte string (compression cbor), as roslibjs's CBOR decoder hands it over.
    form = 'bytes';
    bytes = Buffer.from(data);
  } else {
    form = typeof data;
    bytes = Buffer.alloc(0);
  }

  return { ...fields, data_form: form, data_bytes: bytes.length, data_sha256: createHash('sha256').update(bytes).digest('hex') };
}
