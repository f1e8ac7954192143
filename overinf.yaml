dynamics: {overrides: {pad_stiffness_N_per_m: .inf}}
