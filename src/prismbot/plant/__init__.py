"""Plant identification: a simulated robot from bags, its validation, plants from motor placements."""
