speed: {traffic: {preset: jin2005_fig17, order: shuffled, seed: -1}}
