// Compiled once to build the LibTorch precompiled header that the torch modules reuse.
