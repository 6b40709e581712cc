# A large team on the 1024 x 1024 forest: 50 agents and 1500 tasks. Its first round prices
# bundles over the distance fields of the tasks near each agent and takes seconds even on a
# fast machine (about 4 s of a 4.6 s one-round run on an idle 2-core one), so an interrupt
# arrives mid-round.
name: large-team-1024
seed: 9
runs: 1
map: {image: ../../../assets/maps/forest_1024.png, agent_radius: 0.4}
agents: [[18,16],[1004,25],[23,1007],[1002,1008],[528,528],[1008,528],[48,528],[528,48],[528,1008],[272,240],[752,272],[272,752],[752,784],[496,272],[304,464],[496,784],[1008,784],[976,272],[48,752],[752,1008],[80,304],[336,944],[336,16],[720,560],[752,80],[880,656],[176,912],[144,144],[624,368],[816,432],[208,592],[400,656],[880,880],[656,176],[880,176],[368,336],[208,368],[592,880],[368,144],[16,144],[1008,400],[48,880],[880,48],[880,1008],[112,432],[432,432],[560,688],[688,688],[624,16],[560,144]]
tasks: {initial: 1500}
auction: {method: selective, depth: 9, solver: exact, solve_budget: 20000}
