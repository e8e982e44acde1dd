"""``python -m derivation``: the command line."""

from .interfaces.cli import main_entry

if __name__ == "__main__":
    main_entry()
