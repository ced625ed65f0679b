// roslibjs publisher through a rosbridge server: a plain loop of publish calls, as a user
// writes it. The benchmark's own plain WebSocket subscriber counts what arrives.
// Usage: node pubsub.mjs <ws-uri> <topic> <string|image> <bytes> <total>
// Prints {"sent": <total>} once every publish call has returned, then stays connected until
// it is ended, so nothing still buffered is cut off.
import { Ros, Topic } from 'roslib';

const [uri, topicName, kind, bytesArg, totalArg] = process.argv.slice(2);
const bytes = Number(bytesArg);
const total = Number(totalArg);

const ros = await new Promise((resolve, reject) => {
  const connection = new Ros({ url: uri });
  connection.on('connection', () => resolve(connection));
  connection.on('error', (e) => reject(new Error(`cannot connect to ${uri}: ${e?.message ?? e}`)));
});

const type = kind === 'image' ? 'sensor_msgs/msg/Image' : 'std_msgs/msg/String';
// uint8[] travels as base64, as rosbridge sends it.
const message = kind === 'image'
  ? { header: { stamp: { sec: 0, nanosec: 0 }, frame_id: '' }, height: bytes / 1024, width: 1024,
      encoding: 'mono8', is_bigendian: 0, step: 1024, data: Buffer.alloc(bytes, 7).toString('base64') }
  : { data: 'x'.repeat(bytes) };

const pub = new Topic({ ros, name: topicName, messageType: type });
for (let i = 0; i < total; i++) {
  pub.publish(message);
}
console.log(JSON.stringify({ sent: total }));
setInterval(() => {}, 1000);
