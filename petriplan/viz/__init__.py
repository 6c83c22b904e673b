"""Plots and animations (matplotlib, Agg backend).  Nothing below this layer draws."""
