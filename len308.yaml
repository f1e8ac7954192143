rail: {analysed_length_m: 1e308}
