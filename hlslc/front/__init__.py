"""The front end: grammar and parser (text -> AST) and the lowerer (AST -> typed IR)."""
