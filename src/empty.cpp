// Keeps the fbv library non-empty while its layers are added.
