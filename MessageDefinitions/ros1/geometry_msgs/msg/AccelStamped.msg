Header header
Accel accel
