dynamics: {lateral_creepage_oscillation: {frequency_Hz: 20000}}
