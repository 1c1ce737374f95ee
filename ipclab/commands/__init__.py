"""Subcommands of the ``ipclab`` console command, one module each with ``register`` and ``run`` (see
[ipclab.cli][]); [ipclab.commands.options][] holds what their options share."""
