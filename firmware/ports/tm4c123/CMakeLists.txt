# TM4C123 port (in progress)
