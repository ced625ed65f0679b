Header header
Wrench wrench
