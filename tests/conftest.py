import sys
from pathlib import Path

# The generated package is imported from the tree, as the conformance driver does.
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "generated" / "python"))
