# One reading of a range sensor.
float64 value
string unit "m"
int32[] samples
