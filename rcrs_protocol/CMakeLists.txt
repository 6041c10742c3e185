# rcrs_protocol: the wire. Knows nothing of planning (architecture.md).
rcrs_add_library(rcrs_protocol
  SOURCES entity.cpp
  PUBLIC_LINKS
  PRIVATE_LINKS)
