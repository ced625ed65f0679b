MotionPlanRequest req

float64 blend_radius
