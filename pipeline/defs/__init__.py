"""One small module per asset group."""
