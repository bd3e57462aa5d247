"""Generated test data (code, never committed binaries)."""
