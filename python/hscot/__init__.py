"""hscot: machine teaching of reward functions (Python side: figures; the compiled module will live here too)."""
