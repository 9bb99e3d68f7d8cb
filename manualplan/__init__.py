"""manualplan: from appliance-manual instructions to checked robot task plans."""

__version__ = "0.1.0"
