# ressort::compare — the same scenes in Bullet (issue: comparison harness). The shared scene suite
# lives in compare/scenes/ and is used by tests and tools already.
