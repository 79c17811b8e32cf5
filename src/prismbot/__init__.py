"""prismbot: bag reading, model fitting, evaluation and plots for the Prism bot."""
