// A roslibjs service client (Service.callService): makes one call and reports how it ended.
//   node service-caller.mjs --url ws://… --service /echo --type rossharp_interop/srv/Echo --text "héllo" [--fragment-size N]
// With --fragment-size, it first sends a subscribe carrying fragment_size (roslibjs has no option
// for it; rosbridge applies one from any message to the whole connection), so longer replies
// come as fragments that roslibjs must put back together; the response event then also counts them.
// Events: response {values} when the call succeeded, failed {message} when roslibjs reports a failure.
import { Service } from 'roslib';
import { connect, emit, finish, readOptions, run } from './peer.mjs';

run(async () => {
  const options = readOptions({ service: undefined, type: undefined, text: '', 'fragment-size': 0 });
  const ros = await connect(options.url);
  let fragments = 0;
  if (options['fragment-size'] > 0) {
    // Counts what roslibjs's transport hands its own reassembly, to prove fragments came at all.
    const transport = ros.transport;
    const reassemble = transport.handleRosbridgeFragmentMessage.bind(transport);
    transport.handleRosbridgeFragmentMessage = (message) => {
      fragments++;
      reassemble(message);
    };
    ros.callOnConnection({
      op: 'subscribe',
      id: `fragment-size:${options.service}`,
      topic: `${options.service}/fragment_size`,
      type: 'std_msgs/String',
      fragment_size: options['fragment-size'],
    });
  }
  const service = new Service({ ros, name: options.service, serviceType: options.type });
  await new Promise((resolve) => {
    service.callService(
      { text: options.text },
      (values) => {
        emit('response', options['fragment-size'] > 0 ? { values, fragments } : { values });
        resolve();
      },
      (message) => {
        emit('failed', { message });
        resolve();
      },
    );
  });
  await finish(ros);
});
