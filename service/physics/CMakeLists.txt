# service/physics
