# simulator/ targets (filled by its issue).
