// (empty until written)
