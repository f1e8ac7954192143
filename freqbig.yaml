dynamics: {model: prescribed, prescribed_load: {frequency_Hz: 1e308}}
