speed: {constant_m_per_s: .inf}
