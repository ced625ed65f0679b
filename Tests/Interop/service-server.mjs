// A roslibjs service server, answering an echo request {text} with {text, utf8_bytes}.
//   node service-server.mjs --url ws://… --service /echo --type rossharp_interop/srv/Echo [--mode answer|refuse|throw] [--calls 1]
// answer: Service.advertise, the callback fills the response and returns true.
// refuse: Service.advertise, the callback returns false (a response without values).
// throw:  Service.advertiseAsync, the callback throws (values: the error's text).
// Events: ready (the advertisement made its round trip), request {args}; it exits after --calls calls.
import { Service } from 'roslib';
import { connect, emit, finish, readOptions, roundTrip, run } from './peer.mjs';

const ThrownMessage = 'the roslibjs service refuses this request';

run(async () => {
  const options = readOptions({ service: undefined, type: undefined, mode: ['answer', 'refuse', 'throw'], calls: 1 });

  const ros = await connect(options.url);
  const service = new Service({ ros, name: options.service, serviceType: options.type });
  let answered = 0;
  const answeredOne = () => {
    // Runs after roslibjs has sent the response; the round trip sees it through the bridge.
    setImmediate(async () => {
      if (++answered === options.calls) {
        await roundTrip(ros);
        await finish(ros);
      }
    });
  };

  if (options.mode === 'throw') {
    await service.advertiseAsync(async (request) => {
      emit('request', { args: request });
      answeredOne();
      throw new Error(ThrownMessage);
    });
  } else {
    await service.advertise((request, response) => {
      emit('request', { args: request });
      answeredOne();
      if (options.mode === 'refuse') {
        return false;
      }

      response.text = request.text;
      response.utf8_bytes = Buffer.byteLength(request.text, 'utf8');
      return true;
    });
  }

  await roundTrip(ros);
  emit('ready');
});
