// A roslibjs ROS 1 SimpleActionServer computing Fibonacci (actionlib_tutorials: feedback and
// result carry `sequence`).
//   node ros1-simple-action-server.mjs --url ws://… --server /fibonacci --mode succeed|preempt|abort
//        [--action-name actionlib_tutorials/FibonacciAction] [--goals 1]
// succeed: feedback for every term, then setSucceeded with the sequence.
// preempt: feedback with the first two terms, then waits for a cancel and answers setPreempted.
// abort:   feedback with the first two terms, then setAborted with them.
// Events: ready (its topics made their round trip), goal {goal_id, goal}, cancel_received,
// then succeeded / preempted / aborted {goal_id}; it exits once --goals goals ended.
import { SimpleActionServer } from 'roslib';
import { connect, emit, fibonacci, finish, readOptions, roundTrip, run } from './peer.mjs';

run(async () => {
  const options = readOptions({
    server: undefined,
    'action-name': 'actionlib_tutorials/FibonacciAction',
    mode: ['succeed', 'preempt', 'abort'],
    goals: 1,
  });

  const ros = await connect(options.url);
  const server = new SimpleActionServer({ ros, serverName: options.server, actionName: options['action-name'] });
  let ended = 0;
  let waitingForCancel = false;

  const end = async (outcome, goalId) => {
    emit(outcome, { goal_id: goalId });
    if (++ended === options.goals) {
      await roundTrip(ros);
      await finish(ros);
    }
  };

  server.on('goal', (goal) => {
    const goalId = server.currentGoal.goal_id.id;
    emit('goal', { goal_id: goalId, goal });
    const sequence = fibonacci(goal.order);
    if (options.mode === 'succeed') {
      for (let terms = 2; terms <= sequence.length; terms++) {
        server.sendFeedback({ sequence: sequence.slice(0, terms) });
      }

      server.setSucceeded({ sequence });
      void end('succeeded', goalId);
    } else if (options.mode === 'preempt') {
      server.sendFeedback({ sequence: sequence.slice(0, 2) });
      waitingForCancel = true;
    } else {
      server.sendFeedback({ sequence: sequence.slice(0, 2) });
      server.setAborted({ sequence: sequence.slice(0, 2) });
      void end('aborted', goalId);
    }
  });
  server.on('cancel', () => {
    const goalId = server.currentGoal?.goal_id.id;
    emit('cancel_received', { goal_id: goalId });
    if (waitingForCancel) {
      waitingForCancel = false;
      server.setPreempted();
      void end('preempted', goalId);
    }
  });

  await roundTrip(ros);
  emit('ready');
});
