name: no_expectations
vehicles: {count: 2}
