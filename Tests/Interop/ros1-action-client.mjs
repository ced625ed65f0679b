// A roslibjs ROS 1 actionlib client (ActionClient and Goal over the five actionlib topics).
//   node ros1-action-client.mjs --url ws://… --server /fibonacci --order 5
//        [--action-name actionlib_tutorials/FibonacciAction] [--cancel-after-feedback 2] [--cancel goal|all]
// Like actionlib's waitForServer it sends the goal only once the server's status has been seen.
// --cancel goal cancels with Goal.cancel (publishes {id}); all with ActionClient.cancel (publishes {}).
// Events: server_seen, goal_sent {goal_id}, status {goal_id, status, text} on every change of
// the goal's status, feedback {values}, cancel_sent, result {values, status}.
import { ActionClient, Goal } from 'roslib';
import { connect, emit, finish, readOptions, roundTrip, run } from './peer.mjs';

run(async () => {
  const options = readOptions({
    server: undefined,
    'action-name': 'actionlib_tutorials/FibonacciAction',
    order: Number,
    'cancel-after-feedback': 0,
    cancel: ['goal', 'all'],
  });

  const ros = await connect(options.url);
  const client = new ActionClient({ ros, serverName: options.server, actionName: options['action-name'] });
  await new Promise((resolve) => {
    const poll = setInterval(() => {
      if (client.receivedStatus) {
        clearInterval(poll);
        resolve();
      }
    }, 10);
  });
  emit('server_seen');

  const goal = new Goal({ actionClient: client, goalMessage: { order: options.order } });
  let lastStatus;
  goal.on('status', (status) => {
    if (status.status !== lastStatus) {
      lastStatus = status.status;
      emit('status', { goal_id: status.goal_id?.id, status: status.status, text: status.text });
    }
  });
  let feedbackCount = 0;
  goal.on('feedback', (values) => {
    emit('feedback', { values });
    if (++feedbackCount === options['cancel-after-feedback']) {
      if (options.cancel === 'all') {
        client.cancel();
      } else {
        goal.cancel();
      }

      emit('cancel_sent');
    }
  });
  goal.on('result', async (values) => {
    // roslibjs emits the result's status just before the result.
    emit('result', { values, status: goal.status?.status });
    await roundTrip(ros);
    await finish(ros);
  });
  goal.send();
  emit('goal_sent', { goal_id: goal.goalID });
});
