# tests/behavior
