"""Figures drawn from the JSON/CSV files that the hscot commands write."""
