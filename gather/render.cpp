// Placeholder until the gather lands.
