# Tests for rcrs_protocol/ (filled by its issue).
