zsn_module(NAME agent_policies
  SOURCES policy.cc strategies.cc navigation_loop.cc reasoner_params.cc
  DEPS zsn::sim::api zsn::agent::api zsn::agent::perception zsn::agent::mapping zsn::agent::planning zsn::agent::eam zsn::agent::reasoning
  PRIVATE_DEPS zsn::agent::sbert zsn::agent::diffusion)
# Policies other than the shared loop with a strategy (agent/policies/policy.h): one line each.
zsn_part_kind(policy TARGET zsn_agent_policies NAMESPACE zsn::agent REGISTRY PolicyRegistry
  HEADER agent/policies/policy.h BUILTINS RegisterBuiltinPolicies)
# Goal-selection strategies, each a policy of the shared loop (agent/policies/strategies.h): one line each.
zsn_part_kind(strategy TARGET zsn_agent_policies NAMESPACE zsn::agent REGISTRY StrategyRegistry
  HEADER agent/policies/strategies.h BUILTINS RegisterBuiltinStrategies)
zsn_part(strategy frontier_policy.cc RegisterFrontierStrategies)
zsn_part(strategy eam_policy.cc RegisterEamStrategies)
zsn_part(strategy mhr_policy.cc RegisterMhrStrategy)
zsn_part(strategy esc_policy.cc RegisterEscStrategy)
