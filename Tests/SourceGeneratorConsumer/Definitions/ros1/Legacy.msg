uint8 LEVEL=3
string label
