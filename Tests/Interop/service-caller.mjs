// A roslibjs service client (Service.callService): makes one call and reports how it ended.
//   node service-caller.mjs --url ws://… --service /echo --type rossharp_interop/srv/Echo --text "héllo"
// Events: response {values} when the call succeeded, failed {message} when roslibjs reports a failure.
import { Service } from 'roslib';
import { connect, emit, finish, readOptions, run } from './peer.mjs';

run(async () => {
  const options = readOptions({ service: undefined, type: undefined, text: '' });
  const ros = await connect(options.url);
  const service = new Service({ ros, name: options.service, serviceType: options.type });
  await new Promise((resolve) => {
    service.callService(
      { text: options.text },
      (values) => {
        emit('response', { values });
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
