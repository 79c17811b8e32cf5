"""Designing a Prism bot before it is folded: tasks, the search, its drawings."""
