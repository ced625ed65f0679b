// A roslibjs subscriber (Topic.subscribe): reports the messages it receives, then exits.
//   node topic-subscriber.mjs --url ws://… --topic /chatter --type std_msgs/String [--count 1] [--image 1] [--compression none|png|cbor|cbor-raw]
// Events: ready (the subscription made its round trip), message {…the message; with --image 1
// its data is described by form (base64 or array), length and SHA-256 instead of listed; with
// cbor-raw, {secs, nsecs, bytes} with the serialized bytes as base64}.
import { Topic } from 'roslib';
import { connect, emit, finish, readOptions, roundTrip, run } from './peer.mjs';
import { describeImage } from './payloads.mjs';

run(async () => {
  const options = readOptions({ topic: undefined, type: undefined, count: 1, image: 0, compression: 'none' });
  const ros = await connect(options.url);
  const topic = new Topic({ ros, name: options.topic, messageType: options.type, compression: options.compression });
  let received = 0;
  topic.subscribe(async (message) => {
    emit('message', options.image ? describeImage(message) : options.compression === 'cbor-raw' ? describeRaw(message) : message);
    if (++received === options.count) {
      topic.unsubscribe();
      await finish(ros);
    }
  });

  await roundTrip(ros);
  emit('ready');
});

/** A cbor-raw message: roslibjs hands over rosbridge's {secs, nsecs, bytes} with bytes as a Uint8Array. */
function describeRaw({ secs, nsecs, bytes }) {
  return { secs, nsecs, bytes_form: bytes instanceof Uint8Array ? 'bytes' : typeof bytes, bytes: Buffer.from(bytes).toString('base64') };
}
