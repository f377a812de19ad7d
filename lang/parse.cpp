// Placeholder until the language lands; replaced by the parser.
