"""Training and evaluation of the paper's models (torch). Not needed at serving time."""
