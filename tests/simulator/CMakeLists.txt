# Tests for simulator/ (filled by its issue).
