"""The fins: a fin's trapezoidal planform and its section's data (thickness, lift model, stall)."""
