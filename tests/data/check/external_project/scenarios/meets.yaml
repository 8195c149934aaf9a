# The scenario of the external project fixture: six quadrotors that meet.
name: rendezvous_meets
vehicles: {count: 6}
region: {size: [40, 40, 40]}
stop: {max_rounds: 100}

expect:
  seeds: 3
  success: true
  collisions: 0
  rounds: {max: 60}
