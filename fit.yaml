rail: {analysed_length_m: 49, run_in_length_m: 1}
