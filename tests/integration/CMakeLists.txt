# Tests for integration/ (filled by its issue).
