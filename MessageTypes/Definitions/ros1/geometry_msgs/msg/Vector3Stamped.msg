Header header
Vector3 vector
