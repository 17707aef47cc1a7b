# pkm::analytic — placeholder until the analytic issue lands
