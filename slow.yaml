speed: {constant_m_per_s: 0.001}
