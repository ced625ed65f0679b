Header header
Quaternion quaternion
