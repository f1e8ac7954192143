passages: 900000
