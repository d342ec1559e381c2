target_sources(fascia PRIVATE)
