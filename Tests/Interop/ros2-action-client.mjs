// A roslibjs ROS 2 action client: sends one goal with Action.sendGoal and reports what roslibjs
// hands its callbacks, plus the status of the action_result as it arrived.
//   node ros2-action-client.mjs --url ws://… --action /fibonacci --order 5 [--cancel-after-feedback 2] [--cancel goal|all]
// --cancel goal cancels with Action.cancelGoal(id); all with Action.cancelAllGoals(), which calls
// the action's ROS 2 service <action>/_action/cancel_goal.
// Events: goal_sent {id}, feedback {values}, cancel_sent {id}, then result {values} (succeeded)
// or failed {message} (any other end, as roslibjs reports it), then action_result {status, result, values}.
import { Action } from 'roslib';
import { connect, emit, finish, readOptions, roundTrip, run } from './peer.mjs';

run(async () => {
  const options = readOptions({
    action: undefined,
    type: 'action_tutorials_interfaces/action/Fibonacci',
    order: Number,
    'cancel-after-feedback': 0,
    cancel: ['goal', 'all'],
  });

  const ros = await connect(options.url);
  const action = new Action({ ros, name: options.action, actionType: options.type });

  let feedbackCount = 0;
  const id = action.sendGoal(
    { order: options.order },
    (values) => emit('result', { values }),
    (values) => {
      emit('feedback', { values });
      if (++feedbackCount === options['cancel-after-feedback']) {
        if (options.cancel === 'all') {
          action.cancelAllGoals();
        } else {
          action.cancelGoal(id);
        }

        emit('cancel_sent', { id });
      }
    },
    (message) => emit('failed', { message }),
  );
  emit('goal_sent', { id });

  // roslibjs routes a goal's messages by its id; this listener runs after its own.
  ros.on(id, async (message) => {
    if (message.op === 'action_result') {
      emit('action_result', { status: message.status, result: message.result, values: message.values });
      await roundTrip(ros);
      await finish(ros);
    }
  });
});
