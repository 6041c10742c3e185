# simulator/: the Rescue-SPATAP simulator and the paper's experiments (issue 4), and the loopback mini kernel
# (issue 5). Two sections below, one per issue: edit only your own section.

# ---- Rescue-SPATAP simulator, district sampling, experiments (spatap-experiments) -------------------------

# ---- mini kernel (rcrs-mini-kernel) -----------------------------------------------------------------------
