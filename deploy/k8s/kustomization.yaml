# The brain on Kubernetes:  kubectl apply -k deploy/k8s
# (or kubectl kustomize deploy/k8s to see the manifests). See
# docs/OPERATIONS.md. The admin token comes from an optional Secret:
#   kubectl create secret generic ss2d-admin --from-literal=token=...
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
labels:
  - pairs:
      app.kubernetes.io/part-of: ss2d
    includeSelectors: false
resources:
  - brain-deployment.yaml
  - brain-service.yaml
  - brain-hpa.yaml
configMapGenerator:
  # Strategy files (copies of the top-level strategies/, which kustomize
  # may not read from here), mounted at /etc/ss2d/strategies and loaded
  # with --strategy_dir; the brain reloads them when they change. The
  # deploy_k8s_structure test checks that the copies equal strategies/.
  - name: ss2d-strategies
    files:
      - strategies/baseline.textproto
      - strategies/chain.textproto
      - strategies/rules.textproto
      - strategies/rules_classic.textproto
      - strategies/rules_goal_side_marks.textproto
      - strategies/rules_screen.textproto
      - strategies/rules_screen_block.textproto
      - strategies/rules_receiver.textproto
      - strategies/rules_keeper.textproto
      - strategies/rules_tackle.textproto
      - strategies/rules_tackle_reach.textproto
      - strategies/rules_tackle_danger035.textproto
      - strategies/rules_near_chase.textproto
      - strategies/rules_view_contest.textproto
      - strategies/rules_int_angle.textproto
      - strategies/rules_clear2.textproto
      - strategies/rules_ball_in_view.textproto
      - strategies/rules_scan.textproto
      - strategies/rules_say_ball_only.textproto
      - strategies/rules_attack_support.textproto
      - strategies/rules_cross.textproto
      - strategies/rules_cross_front.textproto
      - strategies/rules_through.textproto
      - strategies/rules_mark_by_line.textproto
      - strategies/rules_mark_by_line_press.textproto
      - strategies/rules_by_line_block.textproto
      - strategies/rules_cutback.textproto
      - strategies/rules_cutback_cross.textproto
      - strategies/rules_mark_by_line_cutback.textproto
      - strategies/chain_attack.textproto
      - strategies/chain_front.textproto
      - strategies/chain_stay.textproto
      - strategies/chain_stay_clear.textproto
      - strategies/chain_stay_support.textproto
      - strategies/chain_stay_fast.textproto
      - strategies/chain_central.textproto
      - strategies/chain_central_shoot.textproto
      - strategies/chain_central_s02.textproto
      - strategies/chain_central_front.textproto
      - strategies/rules_goal_angle.textproto
      - strategies/rules_man_marking.textproto
      - strategies/rules_hb_shape.textproto
      - strategies/rules_hb_attack.textproto
      - strategies/rules_pressed_pass.textproto
      - strategies/rules_front_high.textproto
      - strategies/rules_far50.textproto
      - strategies/rules_talk.textproto
      - strategies/rules_attack_shift12.textproto
      - strategies/rules_box_front.textproto
      - strategies/rules_box_drive.textproto
      - strategies/rules_channel.textproto
      - strategies/rules_channel_block.textproto
      - strategies/rules_s20.textproto
      - strategies/rules_mark.textproto
      - strategies/rules_pass_margin1.textproto
      - strategies/rules_pressed_shot.textproto
      - strategies/rules_shot0.textproto
      - strategies/rules_attack_fresh.textproto
      - strategies/rules_attack_fresh_shot.textproto
      - strategies/rules_s21.textproto
      - strategies/rules_pass_shot.textproto
      - strategies/rules_front_ahead.textproto
      - strategies/rules_nearpost.textproto
      - strategies/rules_goalie2.textproto
      - strategies/rules_reach.textproto
      - strategies/rules_guard_point.textproto
      - strategies/rules_chase_lead.textproto
      - strategies/rules_chase_path.textproto
      - strategies/rules_tackle_wide.textproto
      - strategies/rules_wing_pass.textproto
      - strategies/rules_wing_run.textproto
      - strategies/rules_wing_switch.textproto
      - strategies/rules_stamina_floor.textproto
      - strategies/rules_stamina_pace.textproto
      - strategies/rules_receivers10.textproto
      - strategies/rules_no_staleness.textproto
      - strategies/rules_no_charges.textproto
      - strategies/rules_escape_half.textproto
      - strategies/rules_view_opponents.textproto
      - strategies/rules_view_fresh_players.textproto
      - strategies/rules_s24.textproto
      - strategies/rules_support_near.textproto
      - strategies/rules_look_first.textproto
      - strategies/rules_look_first2.textproto
      - strategies/rules_report_ball.textproto
      - strategies/rules_look_report.textproto
      - strategies/rules_support_high.textproto
      - strategies/rules_front_support.textproto
      - strategies/rules_attack_dribble.textproto
      - strategies/rules_attack_dribble_shot.textproto
      - strategies/rules_defence_pass.textproto
      - strategies/rules_through10.textproto
      - strategies/rules_pass_margin3.textproto
images:
  - name: ss2d-brain
    newName: ss2d-brain
    newTag: latest
