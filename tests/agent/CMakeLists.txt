# Tests for agent/ (filled by its issue).
