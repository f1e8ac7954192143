dynamics: {parameter_set: nope}
