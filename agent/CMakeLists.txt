# agent/ targets (filled by its issue).
