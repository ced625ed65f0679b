Header header
Point point
