// What every roslibjs peer of the interop tests shares: its command line, one JSON line per
// event on stdout, a deadline, the connection, and a round trip through the bridge.
//
// Events are printed as ASCII-only JSON (non-ASCII characters escaped as \uXXXX), so the reading
// side never depends on the console's encoding. Errors go to stderr with a non-zero exit code:
// 1 for a failure, 2 for a bad command line, 3 when the deadline passed.
import { randomUUID } from 'node:crypto';
import { parseArgs } from 'node:util';
import { Ros, Service } from 'roslib';

let closing = false;
let failed = false;

/** A failure whose message says it all; anything else thrown is reported with its stack. */
export class PeerError extends Error {
  constructor(message, code = 1) {
    super(message);
    this.code = code;
  }
}

/** Prints one event: a JSON object with an `event` field, on one line. */
export function emit(event, fields = {}) {
  const json = JSON.stringify({ event, ...fields }).replace(
    /[\u007f-\uffff]/g,
    (c) => '\\u' + c.charCodeAt(0).toString(16).padStart(4, '0'),
  );
  process.stdout.write(json + '\n');
}

/** Ends the process with a message on stderr. */
export function fail(message, code = 1) {
  if (failed) {
    return;
  }

  failed = true;
  closing = true;
  process.stderr.write(`${process.argv[1]?.split(/[\\/]/).pop()}: ${message}\n`);
  process.stdout.write('', () => process.exit(code));
}

/**
 * Reads the command line. `options` maps each option to its default: `undefined` makes it a
 * required string, `Number` a required integer, a number an optional integer, an array of
 * strings a choice among them (the first unless given). `--url` and `--timeout-ms` are always there.
 */
export function readOptions(options) {
  const all = { url: undefined, 'timeout-ms': 20000, ...options };
  let parsed;
  try {
    parsed = parseArgs({
      options: Object.fromEntries(Object.keys(all).map((name) => [name, { type: 'string' }])),
      strict: true,
    }).values;
  } catch (e) {
    throw new PeerError(e.message, 2);
  }

  const result = {};
  for (const [name, fallback] of Object.entries(all)) {
    const given = parsed[name];
    if (given === undefined && (fallback === undefined || fallback === Number)) {
      throw new PeerError(`--${name} is required`, 2);
    }

    if (typeof fallback === 'number' || fallback === Number) {
      const value = given === undefined ? fallback : Number(given);
      if (!Number.isInteger(value)) {
        throw new PeerError(`--${name} must be an integer, not '${given}'`, 2);
      }

      result[name] = value;
    } else if (Array.isArray(fallback)) {
      const value = given ?? fallback[0];
      if (!fallback.includes(value)) {
        throw new PeerError(`--${name} must be one of ${fallback.join(', ')}, not '${value}'`, 2);
      }

      result[name] = value;
    } else {
      result[name] = given ?? fallback;
    }
  }

  // Every peer ends by itself: the test that started it may be gone.
  setTimeout(() => fail(`gave up after ${result['timeout-ms']} ms`, 3), result['timeout-ms']);
  return result;
}

/** Opens a connection to the bridge; a later loss of it ends the process as a failure. */
export async function connect(url) {
  const ros = new Ros({});
  await new Promise((resolve, reject) => {
    ros.on('connection', resolve);
    ros.on('error', (e) => reject(new PeerError(`cannot reach ${url}: ${e?.message ?? e?.error?.message ?? e?.type ?? e}`)));
    ros.connect(url).catch(reject);
  });
  ros.on('close', () => {
    if (!closing) {
      fail('the bridge closed the connection');
    }
  });
  // roslibjs reports here what a message handler threw (and would otherwise drop).
  ros.on('error', (e) => fail(`roslibjs reported an error: ${e?.stack ?? e?.message ?? e}`));
  return ros;
}

/**
 * Resolves once the bridge has handled everything sent before on this connection: it answers a
 * call to a service nobody offers at once, and handles one connection's messages in order.
 */
export function roundTrip(ros) {
  return new Promise((resolve) => {
    const probe = new Service({ ros, name: `/rossharp_interop/probe_${randomUUID()}`, serviceType: 'std_srvs/srv/Empty' });
    probe.callService({}, () => resolve(), () => resolve());
  });
}

/** Closes the connection (waiting a little for the close handshake) and exits with `code`. */
export async function finish(ros, code = 0) {
  closing = true;
  await new Promise((resolve) => {
    const grace = setTimeout(resolve, 2000);
    ros.on('close', () => {
      clearTimeout(grace);
      resolve();
    });
    ros.close();
  });
  process.stdout.write('', () => process.exit(code));
}

/** Runs `main`, turning any exception into a failure with its message. */
export function run(main) {
  const report = (e) => (e instanceof PeerError ? fail(e.message, e.code) : fail(e?.stack ?? String(e)));
  process.on('unhandledRejection', report);
  process.on('uncaughtException', report);
  main().catch(report);
}

/** The Fibonacci sequence of `order`: order + 1 terms, 0, 1, 1, 2, … (as the action servers compute it). */
export function fibonacci(order) {
  const sequence = [0, 1];
  for (let i = 1; i < order; i++) {
    sequence.push(sequence[sequence.length - 1] + sequence[sequence.length - 2]);
  }

  return sequence;
}
