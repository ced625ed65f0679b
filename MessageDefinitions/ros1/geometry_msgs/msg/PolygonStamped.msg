Header header
Polygon polygon
