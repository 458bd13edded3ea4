"""Scene data files (TOML); a package only so that installs ship the .toml files."""
