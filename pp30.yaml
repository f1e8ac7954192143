passages: 1000000000000000000000000000000
irregularities: [{kind: sleeper_flexibility, pinned_pinned_frequency_Hz: 500}]
