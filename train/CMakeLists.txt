# trainer (LibTorch)
