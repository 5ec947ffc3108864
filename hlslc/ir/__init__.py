"""The typed IR: types (`types`), nodes (`nodes`), the intrinsic table and the text printer."""
