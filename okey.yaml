dynamics: {overrides: {nope: 1}}
