rail: {analysed_length_m: 40}
