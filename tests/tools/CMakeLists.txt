# tools tests (being written)
