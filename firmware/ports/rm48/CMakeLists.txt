# RM48 port (in progress)
