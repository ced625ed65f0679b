Header header
Inertia inertia
