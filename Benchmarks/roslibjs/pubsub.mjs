// roslibjs publisher through a rosbridge server: a plain loop of publish calls, as a user
// writes it. The benchmark's own plain WebSocket subscriber counts what arrives.
// Usage: node pubsub.mjs <ws-uri> <topic> <string|image> <bytes> <total> [ros2|ros1]
// (ros1: ROS 1 type names and header, for a real ROS 1 rosbridge; ros2 by default).
// Prints {"sent": <total>} once every publish call has returned, then stays connected until
// it is ended, so nothing still buffered is cut off.
import { Ros, Topic } from 'roslib';

const [uri, topicName, kind, bytesArg, totalArg, dialect = 'ros2'] = process.argv.slice(2);
const bytes = Number(bytesArg);
const total = Number(totalArg);

const ros = await new Promise((resolve, reject) => {
  const connection = new Ros({ url: uri });
  connection.on('connection', () => resolve(connection));
  connection.on('error', (e) => reject(new Error(`cannot connect to ${uri}: ${e?.message ?? e}`)));
});

const ros1 = dialect === 'ros1';
const type = kind === 'image'
  ? (ros1 ? 'sensor_msgs/Image' : 'sensor_msgs/msg/Image')
  : (ros1 ? 'std_msgs/String' : 'std_msgs/msg/String');
const header = ros1 ? { seq: 0, stamp: { secs: 0, nsecs: 0 }, frame_id: '' } : { stamp: { sec: 0, nanosec: 0 }, frame_id: '' };
// uint8[] travels as base64, as rosbridge sends it.
const message = kind === 'image'
  ? { header, height: bytes / 1024, width: 1024,
      encoding: 'mono8', is_bigendian: 0, step: 1024, data: Buffer.alloc(bytes, 7).toString('base64') }
  : { data: 'x'.repeat(bytes) };

const pub = new Topic({ ros, name: topicName, messageType: type });
for (let i = 0; i < total; i++) {
  pub.publish(message);
}
console.log(JSON.stringify({ sent: total }));
setInterval(() => {}, 1000);
