dynamics: {overrides: {rail_mode_count: 1000000000000}}
