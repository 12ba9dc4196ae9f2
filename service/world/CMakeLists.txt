# service/world
