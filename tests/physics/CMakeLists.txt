# tests/physics
