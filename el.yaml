contact: {element_length_m: 1e-310}
