contact: {elements_x: 200, elements_y: 200}
