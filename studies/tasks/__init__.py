"""Task definitions: objects on the table and the expert goals of table 3."""
