CartesianPoint point

duration time_from_start
