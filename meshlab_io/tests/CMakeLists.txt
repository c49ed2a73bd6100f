# tests (below)
