# A fixture of swarm3d_add_scenario_tests (tests/CMakeLists.txt): six quadrotors that meet.
name: rendezvous_meets
vehicles: {count: 6}
region: {size: [40, 40, 40]}
stop: {max_rounds: 100}

expect:
  seeds: 3
  success: true
  collisions: 0
  rounds: {max: 60}
