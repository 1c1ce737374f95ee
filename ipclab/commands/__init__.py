"""Subcommands of the ``ipclab`` console command, one module each (see ``ipclab.cli``)."""
