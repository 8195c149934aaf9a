# Forming a sphere on truncated-octahedral vertices (thesis ch. 2.4): 80 quadrotors agree on the
# grid origin and on its yaw and pitch (eqs. cons1, cons2, "common") (St1), move to the closest
# vertex inside the shape, defined in the agreed frame about the agreed origin (St2), then
# spread inside it (eq. "random coverage", exclusive entry) until every vehicle holds a vertex
# of its own inside the shape (St3). The shape has more vertices than vehicles.
# Run it:  swarm3d run scenarios/shape_sphere.yaml --frames
name: shape_sphere
seed: 1
dt: 0.01

region:
  size: [60, 60, 60]      # m

vehicles:
  count: 80
  profile: quadrotor
  placement:
    kind: uniform
    min_spacing: 1

comms:
  range: 40              # R_c, m: keeps the 80 vehicles one connected graph while they agree

sensing:
  range: 5               # R_s, m: each cell's circumradius

algorithm:
  name: shape
  grid: truncated_octahedron
  neighbourhood: face
  rule: exclusive
  shape: sphere
  radius_m: 20           # x² + y² + z² ≤ r²: about 94 vertices

stop:
  max_rounds: 3000
  max_seconds: 20000

# What `swarm3d check` holds this scenario to. Measured with physics on over 50 trials:
# rounds_to_full 22-69 (median 29.5), no vehicle off the shape.
expect:
  success: true
  off_shape_vehicles: 0
  rounds_to_full: {max: 100}
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
