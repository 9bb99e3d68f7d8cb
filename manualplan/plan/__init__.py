"""The typed task plan, the verb lexicon and the compiler from rule records to steps."""
