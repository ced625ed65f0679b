# A native ROS 1 publisher of 1 MiB sensor_msgs/Image for `Benchmarks real-bridge --rospy PYTHON`:
# what a camera driver does, so the real rosbridge's cost of sending an image to a WebSocket
# subscriber (JSON or cbor) is measured without the cost of receiving it from a WebSocket client.
# Needs rospy and a ROS master (ROS_MASTER_URI); never run in CI.
# Usage: python3 rospy_image_publisher.py <topic> <bytes>
# Publishes probes (encoding "probe") until it reads a line holding a count on stdin, then that
# many images in a plain loop, prints {"sent": <count>} and stays up until stdin closes.
import json
import sys
import threading

import rospy
from sensor_msgs.msg import Image

topic, size = sys.argv[1], int(sys.argv[2])
rospy.init_node('rossharp_bench_images', anonymous=True, disable_signals=True)
publisher = rospy.Publisher(topic, Image, queue_size=100)
go = threading.Event()
total = []


def read_count():
    total.append(int(sys.stdin.readline()))
    go.set()


threading.Thread(target=read_count, daemon=True).start()
probe = Image(encoding='probe')
while not go.wait(0.02):
    publisher.publish(probe)

width = 1024
image = Image(height=size // width, width=width, encoding='mono8', step=width, data=bytes(i * 31 % 256 for i in range(size)))
for _ in range(total[0]):
    publisher.publish(image)
print(json.dumps({'sent': total[0]}), flush=True)
sys.stdin.read()
