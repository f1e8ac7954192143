irregularities: [{kind: roughness, recycle_after: 1e21}]
