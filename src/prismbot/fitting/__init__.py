"""Fitting motion models to collections: the Gaussian table, the network, the Gaussian process, their plots and designs."""
