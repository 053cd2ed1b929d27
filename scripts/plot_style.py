"""What the project's plotting scripts share (scripts/plot_bench.py, scripts/validate_measured.py):
each model's colour and marker, in the order of every legend (the truth first, the floor last), and
the import of matplotlib and numpy, installed from scripts/requirements.txt with pip when missing."""
import importlib
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

MODEL_STYLE = {
    "reference": ("#000000", "*"),
    "precomputed": ("#e377c2", "h"),
    "thesis": ("#d62728", "o"),
    "hoffman-preetham": ("#1f77b4", "s"),
    "nielsen": ("#2ca02c", "^"),
    "preetham": ("#9467bd", "D"),
    "hosek-wilkie": ("#ff7f0e", "v"),
    "cie-clear": ("#17becf", "P"),
    "cie-overcast": ("#8c564b", "p"),
    "none": ("#7f7f7f", "X"),
}
# A model this table does not know yet.
OTHER_STYLE = ("#bcbd22", "d")


def ensure_packages(tool):
    """Imports matplotlib and numpy, installing scripts/requirements.txt with pip when missing."""
    try:
        importlib.import_module("matplotlib")
        importlib.import_module("numpy")
    except ImportError:
        req = os.path.join(HERE, "requirements.txt")
        print(f"{tool}: installing {req} with pip", file=sys.stderr)
        subprocess.check_call([sys.executable, "-m", "pip", "install", "-q", "-r", req])
        importlib.invalidate_caches()
