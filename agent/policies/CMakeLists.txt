zsn_module(NAME agent_policies
  SOURCES policy.cc navigation_loop.cc frontier_policy.cc eam_policy.cc reasoner_params.cc mhr_policy.cc esc_policy.cc
  DEPS zsn::sim::api zsn::agent::perception zsn::agent::mapping zsn::agent::planning zsn::agent::eam zsn::agent::reasoning
  PRIVATE_DEPS zsn::agent::sbert zsn::agent::diffusion)
