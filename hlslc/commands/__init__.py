"""The `hlslc` subcommands: one module per command, each exposing `cmd_NAME(args) -> int`.

Stage: commands, the last one.  A command takes the namespace `hlslc.cli` parsed and does its
work through the stages below it (compiler, layout, runtimes, benchmarks); `hlslc.cli` only
parses the command line, dispatches through its COMMANDS table and turns exceptions into exit
codes.  Invariants: no command imports `hlslc.cli`; their shared helpers (`UsageError`,
`options_from_args`, `write_output`) live in `hlslc.commands.common`; a command raises
`UsageError` for a bad command line (exit 2) and `CompileError` for bad input (exit 1), and
never prints a traceback or exits by itself.

Adding a command: a module here with `cmd_NAME` (a package with a command of its own may keep
that module beside its code, as `hlslc.conform.cli` and `hlslc.scene.command` do), then one
line in each of `hlslc.cli`'s COMMANDS and _SUBCOMMANDS tables; the options can be a function
there or, named "module:add_options", one beside the command.
"""
