# tests/serving
