# Tests for planner/ (filled by its issue).
