contact: {friction: .nan}
