# controllers (models/control): added with the controllers issue
