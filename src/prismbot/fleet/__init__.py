"""Many robots from one file: the fleet file, its launch, its experiment."""
