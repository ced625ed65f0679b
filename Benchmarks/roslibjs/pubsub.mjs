// roslibjs publisher and subscriber through a rosbridge server, on two connections, with the
// same flow window as the .NET rows: at most `window` messages between publish and receipt.
// Usage: node pubsub.mjs <ws-uri> <string|image> <bytes> <warmup> <count> <window>
// Prints one JSON line: {"perSecond": <messages per second of the measured run>}.
import { Ros, Topic } from 'roslib';

const [uri, kind, bytesArg, warmupArg, countArg, windowArg] = process.argv.slice(2);
const bytes = Number(bytesArg);
const warmup = Number(warmupArg);
const count = Number(countArg);
const window = Number(windowArg);

function connect() {
  return new Promise((resolve, reject) => {
    const ros = new Ros({ url: uri });
    ros.on('connection', () => resolve(ros));
    ros.on('error', (e) => reject(new Error(`cannot connect to ${uri}: ${e?.message ?? e}`)));
  });
}

const type = kind === 'image' ? 'sensor_msgs/msg/Image' : 'std_msgs/msg/String';
const topicName = '/bench_roslibjs';
function message(probe) {
  if (kind === 'image') {
    // uint8[] travels as base64, as rosbridge sends it.
    const data = Buffer.alloc(bytes, 7).toString('base64');
    return { header: { stamp: { sec: 0, nanosec: 0 }, frame_id: '' }, height: bytes / 1024, width: 1024,
      encoding: probe ? 'probe' : 'mono8', is_bigendian: 0, step: 1024, data };
  }
  return { data: probe ? 'probe' : 'x'.repeat(bytes) };
}
const isProbe = (m) => (kind === 'image' ? m.encoding === 'probe' : m.data === 'probe');

const subRos = await connect();
const pubRos = await connect();
const sub = new Topic({ ros: subRos, name: topicName, messageType: type });
const pub = new Topic({ ros: pubRos, name: topicName, messageType: type });
const normal = message(false);

let onMessage = () => {};
sub.subscribe((m) => onMessage(m));

// Probe until the subscription is live, so no counted message is published before it.
await new Promise((resolve) => {
  const probe = message(true);
  const timer = setInterval(() => pub.publish(probe), 20);
  onMessage = (m) => {
    if (isProbe(m)) {
      clearInterval(timer);
      resolve();
    }
  };
});

function run(n) {
  return new Promise((resolve) => {
    let sent = 0;
    let received = 0;
    const start = process.hrtime.bigint();
    const pump = () => {
      while (sent < n && sent - received < window) {
        sent++;
        pub.publish(normal);
      }
    };
    onMessage = (m) => {
      if (isProbe(m)) return;
      received++;
      if (received === n) {
        resolve(Number(process.hrtime.bigint() - start) / 1e9);
      } else {
        pump();
      }
    };
    pump();
  });
}

await run(warmup);
const seconds = await run(count);
console.log(JSON.stringify({ perSecond: count / seconds }));
subRos.close();
pubRos.close();
process.exit(0);
