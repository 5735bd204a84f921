# isolation tests (being written)
