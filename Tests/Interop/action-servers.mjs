// roslibjs's Ros.getActionServers: one call to rosapi's action_servers (roslibjs names it
// relative, "rosapi/action_servers", with type rosapi/GetActionServers), reporting how it ended.
//   node action-servers.mjs --url ws://…
// Events: listed {action_servers} when the call succeeded, failed {message} when roslibjs reports a failure.
import { connect, emit, finish, readOptions, run } from './peer.mjs';

run(async () => {
  const options = readOptions({});
  const ros = await connect(options.url);
  await new Promise((resolve) => {
    ros.getActionServers(
      (actionServers) => {
        emit('listed', { action_servers: actionServers });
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
