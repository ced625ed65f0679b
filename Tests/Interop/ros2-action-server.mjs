// A roslibjs ROS 2 action server (Action.advertise) computing Fibonacci.
//   node ros2-action-server.mjs --url ws://… --action /fibonacci --mode succeed|cancel|fail [--goals 1] [--bare 1]
// succeed: feedback for every term, then setSucceeded with the sequence.
// cancel:  feedback with the first two terms, then waits for the client's cancel and answers
//          setCanceled with the partial sequence.
// fail:    feedback with the first two terms, then setFailed.
// --bare 1: setSucceeded and setCanceled are called without a result, as roslibjs allows.
// Events: ready (after the advertisement made its round trip), goal {id, args},
// cancel_received {id}, then succeeded / canceled / failed {id}; it exits once --goals goals ended.
import { Action } from 'roslib';
import { connect, emit, fibonacci, finish, readOptions, roundTrip, run } from './peer.mjs';

run(async () => {
  const options = readOptions({
    action: undefined,
    type: 'action_tutorials_interfaces/action/Fibonacci',
    mode: ['succeed', 'cancel', 'fail'],
    goals: 1,
    bare: 0,
  });

  const ros = await connect(options.url);
  const action = new Action({ ros, name: options.action, actionType: options.type });
  const waitingForCancel = new Map();
  let ended = 0;

  const end = async (outcome, id) => {
    emit(outcome, { id });
    if (++ended === options.goals) {
      // Everything sent has reached the bridge before the connection goes.
      await roundTrip(ros);
      await finish(ros);
    }
  };

  action.advertise(
    (goal, id) => {
      emit('goal', { id, args: goal });
      const sequence = fibonacci(goal.order);
      if (options.mode === 'succeed') {
        for (let terms = 2; terms <= sequence.length; terms++) {
          action.sendFeedback(id, { partial_sequence: sequence.slice(0, terms) });
        }

        action.setSucceeded(id, options.bare ? undefined : { sequence });
        void end('succeeded', id);
      } else if (options.mode === 'cancel') {
        action.sendFeedback(id, { partial_sequence: sequence.slice(0, 2) });
        waitingForCancel.set(id, sequence.slice(0, 2));
      } else {
        action.sendFeedback(id, { partial_sequence: sequence.slice(0, 2) });
        action.setFailed(id);
        void end('failed', id);
      }
    },
    (id) => {
      emit('cancel_received', { id });
      const partial = waitingForCancel.get(id);
      if (partial !== undefined) {
        waitingForCancel.delete(id);
        action.setCanceled(id, options.bare ? undefined : { sequence: partial });
        void end('canceled', id);
      }
    },
  );

  await roundTrip(ros);
  emit('ready');
});
