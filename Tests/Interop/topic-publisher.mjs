// A roslibjs publisher (Topic.publish, which advertises first): publishes one message and exits.
//   node topic-publisher.mjs --url ws://… --topic /chatter --type std_msgs/String --text "héllo"
//   node topic-publisher.mjs --url ws://… --topic /camera --type sensor_msgs/msg/Image --width 1024 --height 1024 [--data-form base64|array] [--frame-id f]
// A text goes out as {data: text}; with --width and --height an image of pattern bytes (payloads.mjs).
// Events: published {…what was sent; an image's data described, not listed}.
import { Topic } from 'roslib';
import { connect, emit, finish, readOptions, roundTrip, run } from './peer.mjs';
import { describeImage, image } from './payloads.mjs';

run(async () => {
  const options = readOptions({
    topic: undefined,
    type: undefined,
    text: '',
    width: 0,
    height: 0,
    'data-form': ['base64', 'array'],
    'frame-id': 'camera',
  });
  const isImage = options.width > 0 && options.height > 0;

  const ros = await connect(options.url);
  const topic = new Topic({ ros, name: options.topic, messageType: options.type });
  const message = isImage
    ? image(options.type, options.width, options.height, options['frame-id'], options['data-form'])
    : { data: options.text };
  topic.publish(message);

  // The bridge has relayed the message once it answers what was sent after it.
  await roundTrip(ros);
  emit('published', isImage ? describeImage(message) : message);
  await finish(ros);
});
