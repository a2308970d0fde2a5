"""``python -m gaitscope`` runs the command line."""

from gaitscope.cli import main

main()
