# A fixture that must fail (WILL_FAIL in tests/CMakeLists.txt): no swarm meets in one round.
name: rendezvous_too_strict
vehicles: {count: 6}
region: {size: [40, 40, 40]}
stop: {max_rounds: 100}

expect:
  success: true
  rounds: {max: 1}
